# expect: 7:1: mu_d: unknown key; this value goes under 'friction.dynamic'
name: symbols
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
mu_d: 0.16
friction: {dynamic: 0.16, static: 0.176}
