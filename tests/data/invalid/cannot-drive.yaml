# expect: 8:14: orientation: sliding friction cannot drive the slider in the negative direction, nor hold it back in the positive one: mu_d F_c / m_S = 9.063 m/s^2 does not exceed |g sin(gamma)| = 9.218 m/s^2
name: steep rod, downward
rod_mass: 2.6 g
slider_mass: 10 g
stroke: 25 um
contact_force: 0.6 N
friction: {dynamic: 0.16, static: 0.5}
orientation: -70 deg
