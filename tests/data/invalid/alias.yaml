# expect: 4:11: rod_mass: anchors (&mass) are not allowed; write the value out
# expect: 5:14: slider_mass: aliases (*mass) are not allowed; write the value out
name: aliases
rod_mass: &mass 2.6 g
slider_mass: *mass
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
