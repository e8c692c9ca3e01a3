# a scene is a map
- [1, 0, 5]
