"""Learning by explanation (ch. 6.4, 7.4): explaining a subtask by its action models,
turning explanations and TCN knowledge into rules, and learning action models from experience."""
