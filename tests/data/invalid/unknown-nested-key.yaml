# expect: 8:3: friction.statik: unknown key; did you mean 'static'?
name: nested typo
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  statik: 0.176
  dynamic: 0.16
