#include "solver/rigid_mass.hpp"

#include <cmath>

namespace hbm {

namespace {
// 3-point Gauss-Legendre rule on [-1, 1].
constexpr double kG3[3] = {-0.7745966692414834, 0.0, 0.7745966692414834};
constexpr double kW3[3] = {5.0 / 9.0, 8.0 / 9.0, 5.0 / 9.0};
constexpr double kHex[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
constexpr double kQuad[4][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}};
}  // namespace

std::array<double, 9> MassMoments::inertia() const {
  const std::array<double, 3> c = {s[0] / m, s[1] / m, s[2] / m};  // relative to o
  std::array<double, 9> Sc{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) Sc[3 * i + j] = S[3 * i + j] - m * c[i] * c[j];
  const double tr = Sc[0] + Sc[4] + Sc[8];
  std::array<double, 9> I{};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) I[3 * i + j] = (i == j ? tr : 0.0) - Sc[3 * i + j];
  return I;
}

void add_solid(MassMoments& mm, const double (*x)[3], double rho) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      for (int k = 0; k < 3; ++k) {
        const double r[3] = {kG3[i], kG3[j], kG3[k]};
        double J[3][3] = {}, p[3] = {};
        for (int a = 0; a < 8; ++a) {
          const double fx = 1 + kHex[a][0] * r[0], fy = 1 + kHex[a][1] * r[1], fz = 1 + kHex[a][2] * r[2];
          const double N = 0.125 * fx * fy * fz;
          const double dN[3] = {0.125 * kHex[a][0] * fy * fz, 0.125 * kHex[a][1] * fx * fz, 0.125 * kHex[a][2] * fx * fy};
          for (int d = 0; d < 3; ++d) {
            p[d] += N * x[a][d];
            for (int q = 0; q < 3; ++q) J[d][q] += x[a][d] * dN[q];
          }
        }
        const double detJ = J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) -
                            J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
                            J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
        mm.add_point(rho * std::abs(detJ) * kW3[i] * kW3[j] * kW3[k], p);
      }
}

void add_shell(MassMoments& mm, const double (*x)[3], double rho, double t) {
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double r[2] = {kG3[i], kG3[j]};
      double a1[3] = {}, a2[3] = {}, p[3] = {};
      for (int a = 0; a < 4; ++a) {
        const double fx = 1 + kQuad[a][0] * r[0], fy = 1 + kQuad[a][1] * r[1];
        for (int d = 0; d < 3; ++d) {
          p[d] += 0.25 * fx * fy * x[a][d];
          a1[d] += 0.25 * kQuad[a][0] * fy * x[a][d];
          a2[d] += 0.25 * kQuad[a][1] * fx * x[a][d];
        }
      }
      const double n[3] = {a1[1] * a2[2] - a1[2] * a2[1], a1[2] * a2[0] - a1[0] * a2[2], a1[0] * a2[1] - a1[1] * a2[0]};
      const double dA = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]) * kW3[i] * kW3[j];
      if (!(dA > 0.0)) continue;  // the collapsed corner of a triangle
      mm.add_point(rho * t * dA, p);
      // ∫ z^2 dz over the thickness, along the unit normal.
      const double inv = 1.0 / std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
      const double c = rho * t * t * t / 12.0 * dA;
      std::array<double, 9> T{};
      for (int d = 0; d < 3; ++d)
        for (int q = 0; q < 3; ++q) T[3 * d + q] = c * n[d] * inv * n[q] * inv;
      mm.add_second(T);
    }
}

void add_line(MassMoments& mm, const double (*x)[3], double rho_a) {
  const double d[3] = {x[1][0] - x[0][0], x[1][1] - x[0][1], x[1][2] - x[0][2]};
  const double L = std::sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2]);
  constexpr double g = 0.5773502691896258;  // 2-point Gauss
  for (const double r : {-g, g}) {
    const double w = 0.5 * (1 + r);
    const double p[3] = {x[0][0] + w * d[0], x[0][1] + w * d[1], x[0][2] + w * d[2]};
    mm.add_point(0.5 * rho_a * L, p);
  }
}

}  // namespace hbm
