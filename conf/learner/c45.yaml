# C4.5 release 8 as Weka's J48 with its defaults (-C 0.25 -M 2): paper 1's learner.
defaults:
  - /schema/learner/c45@_here_
