# error-key: case
# class: missing section
# why: a scalar instead of a mapping of sections
two_streams
