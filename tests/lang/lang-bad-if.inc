// Helper for error-unclosed-if-in-include: an #if left open.
#if (1)
  #declare FromBadInc = 1;
