# expect: 10:39: drive.signal.amplitude: the two-sine signal leaves the stroke: it spans 51.9615 µm peak to peak with A_1 = 20 µm, more than the stroke of 25 µm; the largest A_1 that fits is 9.6225 µm
name: Two-sine beyond the stroke
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  # whatever the mode: the span of a two-sine signal does not depend on its frequency
  signal: {type: two-sine, amplitude: 20 um}
