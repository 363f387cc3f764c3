# Perception core (pure C++, no LCM): femservo::perception. Not yet written (issue 5).
