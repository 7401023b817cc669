# expect: 7:11: friction: must be a mapping with keys dynamic, static, not the number 0.16
name: flat friction
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: 0.16
