# expect: 8:14: orientation: '200 deg' is out of range: the rod angle gamma lies within -180 deg .. 180 deg
name: orientation-beyond-180
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
orientation: 200 deg
