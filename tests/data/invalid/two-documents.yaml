# expect: 3:1: a motor file holds one YAML document; a second one starts here
name: first
---
name: second
