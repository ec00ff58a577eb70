"""Figure rendering: one module per figure, a shared style. Figure code never simulates."""
