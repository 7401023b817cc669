# expect: 10:39: drive.signal.frequency: '2 GHz' is out of range: the two-sine signal is simulated from 1e-6 Hz to 1e9 Hz
name: a two-sine fundamental beyond what is simulated, refused by every command
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
contact_force: 1 N
friction: {dynamic: 0.16, static: 0.176}
drive:
  slip_slip_kappa: 2.0
  signal: {type: two-sine, frequency: 2 GHz}
