namespace sinew { int bird_leg_placeholder() { return 0; } }
