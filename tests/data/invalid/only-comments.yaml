# expect: 1:1: the file holds only comments (lines that start with '#'); a motor file is a mapping such as 'name: My motor'
