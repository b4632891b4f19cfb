trials: &t [2, *t]
name: &n {a: *n}
