# expect: 10:13: requirements.max_step: min_step '60 um' exceeds max_step '10 um', so that no step meets both; make max_step at least min_step (or swap them)
name: step bounds
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements:
  min_step: 60 um
  max_step: 10 um
