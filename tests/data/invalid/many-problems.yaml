# expect: 7:11: rod_mass: 2.6 has no unit
# expect: 9:9: stroke: '25 g' is a mass
# expect: 11:12: friction.dynamic: a friction coefficient is a plain number such as 0.16, not 'low'
# expect: 13:1: colour: unknown key
# problems: 4
name: all at once
rod_mass: 2.6
slider_mass: 1.4 g
stroke: 25 g
friction:
  dynamic: low
  static: 0.176
colour: red
contact_force: 1 N
