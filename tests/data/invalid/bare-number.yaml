# expect: 4:14: slider_mass: 1.4 has no unit; write it with one, such as '1.4 kg' or '1.4 g'
name: no unit
rod_mass: 2.6 g
slider_mass: 1.4
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
