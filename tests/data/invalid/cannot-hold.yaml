# expect: 9:14: orientation: stiction cannot hold the slider
# expect: slides off in the negative direction
name: steep rod
rod_mass: 2.6 g
slider_mass: 10 g
stroke: 25 um
contact_force: 0.2 N
friction: {dynamic: 0.16, static: 0.176}
orientation: 80 deg
