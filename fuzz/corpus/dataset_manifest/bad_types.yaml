name: [1, 2]
max_disparity: wide
splits: {a: 1}
