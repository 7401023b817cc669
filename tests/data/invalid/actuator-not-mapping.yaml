# expect: 8:11: actuator: must be a mapping with keys max_frequency, max_acceleration, not a list
name: actuator-not-mapping
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
actuator: [5 kHz, 3000 m/s^2]
