# expect: 5:9: stroke: '1 m**9**9**9': the unit 'm**9**9**9' has a power of a power; expected a length such as '25 um'
name: power tower
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 1 m**9**9**9
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
