format: pkm-machine/1
name: x
,
