# generic YAML the tree must take (not a model)
list:
  - 1
  - [2, 3, {a: b}]
  - - nested
    - "double \t quoted \u00e9 \x41"
text: |
  two
  lines
folded: >-
  one
  line
empty:
"": empty key
