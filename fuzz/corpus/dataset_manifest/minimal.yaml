name: x
splits: [a, b]
