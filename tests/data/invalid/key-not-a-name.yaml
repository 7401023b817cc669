# expect: 8:1: keys must be names, not the number 1
name: key-not-a-name
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
1: one
