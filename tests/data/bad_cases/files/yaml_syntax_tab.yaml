# error-key: case
# class: yaml hostile
# why: a tab used for indentation
scene:
	name: two_streams
