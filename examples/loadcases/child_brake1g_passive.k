*KEYWORD
*TITLE
child_brake1g_passive: child6 passive on the booster, brake1g
*INCLUDE
../../hbm_meshes/child6/child6.k
*INCLUDE
child6_booster_env.k
$ the hands held to the booster (about 100 N); delete this include to free them
*INCLUDE
child6_booster_hands.k
*LOAD_BODY_X
      9001        1.
*DEFINE_CURVE_TITLE
body load X (mm/ms^2): gravity and the pulse
      9001         0        1.        1.
                  0.      0.001703488623
                300.      0.001703488623
                500.     -0.007957475434
               1100.     -0.007957475434
               2100.     -0.007957475434
*LOAD_BODY_Z
      9002        1.
*DEFINE_CURVE_TITLE
body load Z (mm/ms^2): gravity and the pulse
      9002         0        1.        1.
                  0.      0.009660964057
                300.      0.009660964057
                500.       0.01136445268
               1100.       0.01136445268
               2100.       0.01136445268
*CONTROL_TERMINATION
     1100.
*DATABASE_GLSTAT
        1.
*DATABASE_NODOUT
        1.
*DATABASE_BINARY_D3PLOT
       20.
*END
