# cli/: livemail(1), the command line.
bin_PROGRAMS += livemail
livemail_SOURCES = cli/livemail.c cli/cli.h cli/cli_input.c cli/cmd_mask.c cli/cmd_store.c cli/cmd_db.c cli/cmd_run.c
livemail_SOURCES += cli/cmd_adapt.c cli/cmd_say.c
livemail_SOURCES += cli/cmd_fap.c
livemail_SOURCES += cli/cli_env.c
