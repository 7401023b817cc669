# expect: 5:9: stroke: '25 g' is a mass; expected a length such as '25 um'
name: grams for a stroke
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 g
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
