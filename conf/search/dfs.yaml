# Guidepost-tracking depth-first search (paper 1 Fig. 4); see locomo/search/config.py for meanings.
defaults:
  - /schema/search/dfs@_here_
