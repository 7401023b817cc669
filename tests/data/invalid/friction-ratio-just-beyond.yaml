# expect: 7:35: friction.static: mu_0 = 16.000001 is 100.00001 times mu_d = 0.16; this tool takes static friction of at most 100 times the sliding friction (real contacts: 1 to about 2), beyond which start-up times lose their digits
# (not 'mu_0 = 16 is 100 times mu_d', which 16 itself is, and is taken)
name: Friction ratio just beyond
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: 25 um
friction: {dynamic: 0.16, static: 16.000001}
contact_force: 1 N
