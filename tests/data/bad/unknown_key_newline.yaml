# a quoted key holding a newline: the message must still be one line
controller:
  "kc\nkt": 0.4
