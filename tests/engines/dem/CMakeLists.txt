# dem engine tests
