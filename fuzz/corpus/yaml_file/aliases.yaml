a: &a [x, x, x]
b: &b [*a, *a, *a]
c: [*b, *b]
