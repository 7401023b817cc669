# problems: 4
# expect: 7:11: rod_mass: 2.6 has no unit; write it with one, such as '2.6 kg' or '2.6 g'
# expect: 8:14: slider_mass: aliases (*mass) are not allowed; write the value out
# expect: 10:3: keys must be names, not a list
# expect: 12:1: stroke: duplicate key (first written at line 9)
name: Several kinds of problem, all reported at once
rod_mass: 2.6
slider_mass: *mass
stroke: 25 um
? [a, b]
: 1
stroke: 30 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
