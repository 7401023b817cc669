# expect: 5:9: stroke: '25' has no unit; write it with one, such as '25 m' or '25 um'
name: quoted number
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: "25"
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
