# expect: 3:1: ROD_MASS: unknown key; did you mean 'rod_mass'?
name: a key in capitals
ROD_MASS: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
