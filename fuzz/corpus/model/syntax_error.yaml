name: runner2d
body: {mass: 61, height: [1.66
