name: s=-secontroq_gro½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½½wller_model.di;cret plant..nanof.fset_m=[0,0,-0.01à]
