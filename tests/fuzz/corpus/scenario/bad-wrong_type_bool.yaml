# only true or false
output:
  video: yes
