# expect: 2:7: name: must be text, not the number 2013; quote it
name: 2013
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
