# scikit-learn's CART (DecisionTreeClassifier, criterion=entropy), for comparison with C4.5.
defaults:
  - /schema/learner/cart@_here_
