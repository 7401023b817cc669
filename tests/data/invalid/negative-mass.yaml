# expect: 4:11: rod_mass: '-2.6 g' is out of range: a mass must be positive
# expect: 5:14: slider_mass: '0 g' is out of range: a mass must be positive
name: negative mass
rod_mass: -2.6 g
slider_mass: 0 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
