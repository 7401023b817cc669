# expect: 9:19: requirements.min_smoothness: a smoothness is a plain number such as 1.0, not '1 mm/s'
name: requirement-smoothness-unit
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_smoothness: 1 mm/s
