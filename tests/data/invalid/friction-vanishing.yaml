# expect: 8:16: contact_force: mu_d F_c / m_S = 7.045e-298 m/s^2 is below the accelerations this tool computes with (at least 1e-6 m/s^2); check contact_force, slider_mass and friction.dynamic
# (the steps, periods and start-up times would underflow and overflow: nan in a table)
name: Vanishing friction
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
friction: {dynamic: 1e-300, static: 1e-300}
contact_force: 1 N
