# expect: 11:16: drive.signal.harmonics: applies to the fourier signal, not to two-sine
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: two-sine
    harmonics: 3
