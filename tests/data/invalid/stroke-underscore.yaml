# expect: 5:9: stroke: '25_000 nm': a number has no underscores; write '25000 nm'
name: digits grouped with underscores
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25_000 nm
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
