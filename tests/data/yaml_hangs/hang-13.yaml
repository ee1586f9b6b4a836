"nnnnnnnnnnnnnnnnn""""""""m]
rnnnnnnnnnnnnnnnnnnnnnnnnn""", Y, #]}
   fo0rma one

par}
