# expect: 8:12: friction.dynamic: a friction coefficient is a plain number such as 0.16, not '0.16'; write it without quotes
name: quoted mu
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  dynamic: "0.16"
  static: 0.176
