# expect: 9:9: requirements.mode: a list is not one of discrete-stick-slip, continuous-stick-slip, discrete-slip-slip or continuous-slip-slip
name: requirement-mode-list
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  mode: [continuous-slip-slip, discrete-slip-slip]
