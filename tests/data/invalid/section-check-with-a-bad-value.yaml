# expect: 13:3: friction.colour: unknown key; expected one of: dynamic, static
# expect: 15:11: friction.static: mu_0 = 0.1 is below mu_d = 0.16; static friction is at least the sliding friction (mu_0 >= mu_d)
# expect: 18:13: requirements.max_step: min_step '0.04 mm' exceeds max_step '30 um'
# expect: 19:14: requirements.direction: 'up' is not one of positive, negative or both
# problems: 4
# A section's checks between its values were said only once every value of it was valid
name: section checks beside a bad value
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  colour: red
  dynamic: 0.16
  static: 0.1
requirements:
  min_step: 0.04 mm
  max_step: 30 um
  direction: up
