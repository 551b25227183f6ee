name: &n runner
body: *n
segments: {<<: *n}
