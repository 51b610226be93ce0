# error-key: case
# class: missing section
# why: an empty file
