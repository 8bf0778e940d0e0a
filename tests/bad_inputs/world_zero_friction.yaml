name: t
floor: {mu: 0}
