# expect: 6:1: stroke: duplicate key (first written at line 5)
name: twice
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
stroke: 30 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
