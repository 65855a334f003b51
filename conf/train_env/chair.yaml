# The environment the training motion library is executed in (paper 1: 120 mm chair, flat floor).
# Kept apart from `env` so that changing the searched environment never changes training data ids.
defaults:
  - /env/chair@_here_
