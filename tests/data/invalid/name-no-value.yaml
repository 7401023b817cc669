# expect: 2:6: name: must be text, not an empty value; e.g. 'name: My motor'
name:
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
