# expect: 6:9: stroke: tags (tag:yaml.org,2002:str) are not allowed; write the plain value
# expect: 7:16: contact_force: tags (!force) are not allowed; write the plain value
name: tags
rod_mass: 2.6 g
slider_mass: 1.4 g
stroke: !!str 25 um
contact_force: !force 1 N
friction: {dynamic: 0.16, static: 0.176}
