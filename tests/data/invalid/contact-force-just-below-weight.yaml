# expect: 7:16: contact_force: the slider lifts off the rod: F_c = F_M - m_S g cos(gamma) = -4e-6 N; F_M must exceed 0.013734 N
# (the limit with the digits that tell it from the 13.73 mN written)
name: Weak magnet, almost
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 13.73 mN
friction: {dynamic: 0.16, static: 0.176}
