# expect: 6:16: contact_force: the slider lifts off the rod: F_c = F_M - m_S g cos(gamma) = -0.003734 N; F_M must exceed 0.01373 N
name: weak magnet
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 10 mN
friction: {dynamic: 0.16, static: 0.176}
