# expect: 9:12: friction.dynamic: a friction coefficient is a plain number such as 0.16, not '0b1'; write 1 (YAML 1.2 has no binary numbers)
# problems: 1
name: a binary number, YAML 1.1's and not 1.2's
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  dynamic: 0b1
  static: 0.176
