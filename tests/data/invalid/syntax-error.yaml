# expect: 3:11: invalid YAML: the list begun with '[' here is not closed; end it with ']'
name: unclosed [list
friction: [0.16, 0.176
