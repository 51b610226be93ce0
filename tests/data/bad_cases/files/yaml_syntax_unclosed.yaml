# error-key: case
# class: yaml hostile
# why: an unclosed flow mapping
scene: {name: two_streams
gas: {n: 20}
