# expect: 9:3: requirements.max_start_time: unknown key; did you mean 'max_startup_time'?
name: requirement-key-typo
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  max_start_time: 2 ms
