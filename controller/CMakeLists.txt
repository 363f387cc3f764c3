# Controller core (pure C++, no LCM): femservo::control. Not yet written (issue 7).
