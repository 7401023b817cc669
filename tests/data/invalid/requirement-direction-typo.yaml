# expect: 10:14: requirements.direction: 'bothways' is not one of positive, negative or both; did you mean 'both'?
name: requirement-direction-typo
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_velocity: 30 mm/s
  direction: bothways
