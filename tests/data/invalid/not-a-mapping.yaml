# expect: 2:1: a motor file is a mapping of keys such as 'name: My motor', not a list
- name: a list
- rod_mass: 2.6 g
