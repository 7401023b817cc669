# expect: 11:16: drive.signal.harmonics: 1000 is out of range: the Fourier series needs at least 1 harmonic, and at most 100
name: signal case
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  signal:
    type: fourier
    harmonics: 1000
