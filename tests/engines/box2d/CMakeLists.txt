# box2d engine tests
