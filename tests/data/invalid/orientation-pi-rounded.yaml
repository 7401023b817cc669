# expect: 8:14: orientation: '3.1415926536 rad' is out of range: the rod angle gamma lies within -180 deg .. 180 deg; 3.1415926536 rad is pi rounded, just beyond 180 deg: write '180 deg'
name: pi rounded up to ten decimals
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
orientation: 3.1415926536 rad
