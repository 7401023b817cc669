# expect: 8:14: orientation: '30 m' is not an angle; expected an angle such as '0 deg'
name: metres of angle
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
orientation: 30 m
