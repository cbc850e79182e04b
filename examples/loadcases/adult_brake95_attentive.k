*KEYWORD
*TITLE
adult_brake95_attentive: adult50m driver, attentive, brake95
*INCLUDE
../../hbm_meshes/adult50m/adult50m.k
*INCLUDE
../../hbm_meshes/adult50m/adult50m_active_attentive.k
*INCLUDE
adult50m_driver_env.k
*LOAD_BODY_X
      9001        1.
*DEFINE_CURVE_TITLE
body load X (mm/ms^2): gravity and the pulse
      9001         0        1.        1.
                  0.     0.0008549978364
                300.     0.0008549978364
               537.5     -0.008608851796
               1800.     -0.008608851796
               2800.     -0.008608851796
*LOAD_BODY_Z
      9002        1.
*DEFINE_CURVE_TITLE
body load Z (mm/ms^2): gravity and the pulse
      9002         0        1.        1.
                  0.      0.009772669988
                300.      0.009772669988
               537.5       0.01060064954
               1800.       0.01060064954
               2800.       0.01060064954
*CONTROL_TERMINATION
     1800.
*DATABASE_GLSTAT
        1.
*DATABASE_NODOUT
        1.
*DATABASE_BINARY_D3PLOT
       20.
*END
