*KEYWORD
*TITLE
adult_AUT_inattentive: adult50m driver, inattentive, AUT
*INCLUDE
../../hbm_meshes/adult50m/adult50m.k
*INCLUDE
../../hbm_meshes/adult50m/adult50m_active_inattentive.k
*INCLUDE
adult50m_driver_env.k
*LOAD_BODY_X
      9001        1.
*DEFINE_CURVE_TITLE
body load X (mm/ms^2): gravity and the pulse
      9001         0        1.        1.
                  0.     0.0008549978364
                300.     0.0008549978364
                400.     -0.003129780956
                900.     -0.003129780956
               1050.     -0.009106949145
               1800.     -0.009106949145
               2800.     -0.009106949145
*LOAD_BODY_Z
      9002        1.
*DEFINE_CURVE_TITLE
body load Z (mm/ms^2): gravity and the pulse
      9002         0        1.        1.
                  0.      0.009772669988
                300.      0.009772669988
                400.       0.01012129296
                900.       0.01012129296
               1050.       0.01064422742
               1800.       0.01064422742
               2800.       0.01064422742
*CONTROL_TERMINATION
     1800.
*DATABASE_GLSTAT
        1.
*DATABASE_NODOUT
        1.
*DATABASE_BINARY_D3PLOT
       20.
*END
