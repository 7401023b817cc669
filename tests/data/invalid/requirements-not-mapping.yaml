# expect: 8:15: requirements: must be a mapping with keys min_velocity, max_startup_time, min_smoothness, max_frequency, min_step, max_step, mode, direction, not 'fast'
name: requirements-not-mapping
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
requirements: fast
