#
  g: [0, 0+, 5]
,parts:
  - namú≈ frammesh:: [ 