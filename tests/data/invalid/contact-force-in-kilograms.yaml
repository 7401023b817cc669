# expect: 6:16: contact_force: '0.1 kg' is a mass; expected a force such as '1 N'
name: contact-force-in-kilograms
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 0.1 kg
friction: {dynamic: 0.16, static: 0.176}

