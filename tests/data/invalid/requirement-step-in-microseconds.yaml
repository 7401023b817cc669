# expect: 9:13: requirements.min_step: '10 us' is a time; expected a length such as '25 um'
name: requirement-step-in-microseconds
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_step: 10 us
