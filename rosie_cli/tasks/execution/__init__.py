"""The execution cycle (Algorithm 1, ch. 6.2.3) and what it runs on: the task stack, the
body, the mind, goal selection, and the choice of the next subtask (policy, plan, search)."""
