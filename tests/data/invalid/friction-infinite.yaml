# expect: 7:35: friction.static: a friction coefficient must be a finite number such as 0.16, not .inf
name: infinite stiction
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: .inf}
