# expect: 5:9: stroke: '25 um)': the unit 'um)' has a ')' without a '(' before it; expected a length such as '25 um'
name: a parenthesis closed but not opened
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um)
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
