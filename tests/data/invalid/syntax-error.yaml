# expect: 4:1: invalid YAML: did not find expected ',' or ']'
name: unclosed [list
friction: [0.16, 0.176
