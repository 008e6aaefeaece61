sphere { 0, 1
  foo
}
