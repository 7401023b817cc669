# problems: 3
# expect: 9:11: friction: aliases (*f) are not allowed; write the value of &f (line 3) out here
f: &f {dynamic: 0.16, static: 0.176}
name: An alias of a mapping, told where the mapping is
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: *f
