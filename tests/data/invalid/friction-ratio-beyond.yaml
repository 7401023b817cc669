# expect: 7:35: friction.static: mu_0 = 1e6 is 1e12 times mu_d = 1e-6; this tool takes static friction of at most 100 times the sliding friction (real contacts: 1 to about 2), beyond which start-up times lose their digits
# (continuous slip-slip at kappa = 1e12 took ~1e23 periods to start up: p_q = -2^63)
name: Friction ratio beyond
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
friction: {dynamic: 1e-6, static: 1e6}
contact_force: 1 N
drive: {slip_slip_kappa: 1e12}
