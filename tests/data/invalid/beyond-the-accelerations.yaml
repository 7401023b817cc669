# expect: 6:16: contact_force: mu_0 F_c / m_S = 1.76e16 m/s^2 is beyond the accelerations this tool computes with (at most 1e12 m/s^2); check the units of contact_force and slider_mass
name: a nanogram slider pressed with 100 kN
rod_mass: 2.6 g
slider_mass: 1e-9 g
stroke: 25 um
contact_force: 1e5 N
friction: {dynamic: 0.16, static: 0.176}
