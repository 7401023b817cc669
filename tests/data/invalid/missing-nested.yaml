# expect: 7:1: friction.static: required; add it, e.g. 'static: 0.176'
name: half friction
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction:
  dynamic: 0.16
