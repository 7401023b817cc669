# expect: 8:16: contact_force: the slider does not press on the rod: F_M = 0 N balances m_S g cos(gamma) = 0 N, so F_c = 0; F_M must be larger
# (cos 90 deg is 6e-17 in floating point: F_c came out as -8.4e-19 N)
name: Nothing presses
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
orientation: 90 deg
contact_force: 0 N
friction: {dynamic: 0.16, static: 0.176}
