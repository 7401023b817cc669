# expect: 10:11: friction.static: mu_0 = 0.15999999999 is below mu_d = 0.16; static friction is at least the sliding friction (mu_0 >= mu_d)
# (the coefficients with the digits that tell them apart, not 'mu_0 = 0.16 is below mu_d = 0.16')
name: static just below dynamic
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  dynamic: 0.16
  static: 0.15999999999
