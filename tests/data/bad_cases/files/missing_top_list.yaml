# error-key: case
# class: missing section
# why: a list instead of a mapping of sections
- scene
- gas
