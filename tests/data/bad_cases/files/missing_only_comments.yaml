# error-key: case
# class: missing section
# why: comments only
# nothing here
