# expect: 10:9: requirements.mode: 'continous-slip-slip' is not one of
# expect: did you mean 'continuous-slip-slip'?
name: requirement typo
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  mode: continous-slip-slip
