# expect: 1:1: the file is empty; a motor file is a mapping such as 'name: My motor'
