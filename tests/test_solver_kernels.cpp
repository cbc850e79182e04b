// Lane kernels and scheduling helpers shared by the batched solid elements.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "elements/lanes.hpp"
#include "solver/chunking.hpp"
#include "solver/tensor.hpp"

namespace hbm {
namespace {

TEST(LaneKernels, CubeRootMatchesLibmOverThirtyDecades) {
  // Three Halley steps from the exponent-thirds guess: a few ulp from
  // std::cbrt. 8 ulp (1.8e-15 relative) bounds the rounding of the last
  // Halley quotient; a missed step would leave errors near 1e-6.
  const double tol = 8 * std::numeric_limits<double>::epsilon();
  double worst = 0.0;
  for (double v = 1e-15; v < 1e15; v *= 1.0137) {
    const Lanes in{v, 1.7 * v, 2.9 * v, 0.61 * v};
    const Lanes out = cbrt_lanes(in);
    for (int l = 0; l < kLanes; ++l) worst = std::max(worst, std::abs(out[l] / std::cbrt(in[l]) - 1.0));
  }
  EXPECT_LT(worst, tol);
}

TEST(LaneKernels, CubeRootOfNonPositiveLanesIsZero) {
  const Lanes out = cbrt_lanes(Lanes{-8.0, 0.0, 8.0, -1e-300});
  EXPECT_EQ(out[0], 0.0);
  EXPECT_EQ(out[1], 0.0);
  EXPECT_NEAR(out[2], 2.0, 4e-16);  // a few ulp of 2
  EXPECT_EQ(out[3], 0.0);
}

TEST(LaneKernels, LaneHughesWingetAndRotationEqualScalarOnes) {
  // The lane and scalar forms are the same template; they may differ only by
  // where the compiler contracts a*b+c into one FMA (vector and scalar code
  // are contracted separately): a few ulp of the largest term, 1e-14 here
  // for entries of magnitude <= 5 (R is orthogonal).
  const Lanes wx{0.1, -0.3, 1e-8, 2.0}, wy{0.2, 0.0, -1e-8, -1.0}, wz{-0.05, 0.4, 3e-9, 0.5};
  Lanes R[9];
  hughes_winget<Lanes>(wx, wy, wz, R);
  const Lanes s[6] = {{1, 2, 3, 4}, {-1, 0.5, 2, 1}, {0.3, 0.1, -2, 0}, {0.2, -0.4, 1, 3}, {0, 1, 2, -1}, {5, 0, -1, 2}};
  Lanes rs[6];
  rotate_sym(R, s, rs);
  for (int l = 0; l < kLanes; ++l) {
    const Mat3 Rs = hughes_winget(wx[l], wy[l], wz[l]);
    for (int c = 0; c < 9; ++c) EXPECT_NEAR(R[c][l], Rs[c], 1e-15);  // |R_ij| <= 1
    const Sym6 r = rotate(Rs, Sym6{s[0][l], s[1][l], s[2][l], s[3][l], s[4][l], s[5][l]});
    EXPECT_NEAR(rs[0][l], r.xx, 1e-14);
    EXPECT_NEAR(rs[1][l], r.yy, 1e-14);
    EXPECT_NEAR(rs[2][l], r.zz, 1e-14);
    EXPECT_NEAR(rs[3][l], r.xy, 1e-14);
    EXPECT_NEAR(rs[4][l], r.yz, 1e-14);
    EXPECT_NEAR(rs[5][l], r.zx, 1e-14);
  }
}

TEST(ChunkSize, GrowsWithTheModelWithinBounds) {
  EXPECT_EQ(default_chunk_size(0), 64);
  EXPECT_EQ(default_chunk_size(5000), 64);
  EXPECT_EQ(default_chunk_size(100000), 512);   // 100000/128 = 781 -> 512
  EXPECT_EQ(default_chunk_size(1000000), 4096); // 7812 -> 4096, clamped
  EXPECT_EQ(default_chunk_size(100000000), 4096);
}

}  // namespace
}  // namespace hbm
