# expect: 8:14: orientation: sliding friction cannot drive the slider in the negative direction
name: steep rod, downward
rod_mass: 2.6 g
slider_mass: 10 g
stroke: 25 um
contact_force: 0.6 N
friction: {dynamic: 0.16, static: 0.5}
orientation: -70 deg
