# expect: 9:18: requirements.max_frequency: '0 Hz' is out of range: must be positive
name: requirement-zero-frequency
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  max_frequency: 0 Hz
