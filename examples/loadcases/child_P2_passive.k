*KEYWORD
*TITLE
child_P2_passive: child6 passive on the booster, P2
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
                500.      0.001703488623
               2200.      0.001703488623
               2700.      0.001703488623
               3700.      0.001703488623
*LOAD_BODY_Y
      9002        1.
*DEFINE_CURVE_TITLE
body load Y (mm/ms^2): gravity and the pulse
      9002         0        1.        1.
                  0.                  0.
                300.                  0.
                500.           -0.002943
               2200.           -0.005886
               2700.           -0.005886
               3700.           -0.005886
*LOAD_BODY_Z
      9003        1.
*DEFINE_CURVE_TITLE
body load Z (mm/ms^2): gravity and the pulse
      9003         0        1.        1.
                  0.      0.009660964057
                300.      0.009660964057
                500.      0.009660964057
               2200.      0.009660964057
               2700.      0.009660964057
               3700.      0.009660964057
*CONTROL_TERMINATION
     2700.
*DATABASE_GLSTAT
        1.
*DATABASE_NODOUT
        1.
*DATABASE_BINARY_D3PLOT
       20.
*END
