# expect: 6:16: contact_force: 'nan N' does not start with a number; expected a force such as '1 N'
name: nan force
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: nan N
friction: {dynamic: 0.16, static: 0.176}
