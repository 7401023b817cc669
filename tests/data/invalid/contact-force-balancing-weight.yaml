# expect: 7:16: contact_force: the slider does not press on the rod: F_M = 0.013734 N balances m_S g cos(gamma) = 0.013734 N, so F_c = 0; F_M must be larger
# (F_M is exactly 1.4 g x 9.81 m/s^2; F_c comes out as -1.7e-18 N, which is rounding)
name: Balancing magnet
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 13.734 mN
friction: {dynamic: 0.16, static: 0.176}
