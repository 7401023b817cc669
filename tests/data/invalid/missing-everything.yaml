# expect: 1:1: rod_mass: required; add it, e.g. 'rod_mass: 2.6 g'
# expect: 1:1: friction: required; add it, e.g. 'friction: {dynamic: 0.16, static: 0.176}'
# problems: 5
name: only a name
