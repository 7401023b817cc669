# expect: 5:9: stroke: 25e-6 has no unit; write it with one, such as '25e-6 m' or '25e-6 um'
name: a stroke in metres without its unit
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25e-6
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
