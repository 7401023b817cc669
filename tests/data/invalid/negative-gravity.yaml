# expect: 8:10: gravity: '-9.81 m/s^2' is out of range: g must not be negative
name: antigravity
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
gravity: -9.81 m/s^2
