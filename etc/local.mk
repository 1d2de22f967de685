# etc/: the sample configuration, installed as $(sysconfdir)/livemail.conf.sample.
dist_sysconf_DATA = etc/livemail.conf
# The installed copy names this build's data folder, the programs' default
# ($localstatedir/lib/livemail, livemail(1)), not the sample's /var one.
install-data-hook: install-livemail-conf-datadir
install-livemail-conf-datadir:
	sed 's|^data-dir .*|data-dir "$(localstatedir)/lib/livemail"|' \
	    "$(DESTDIR)$(sysconfdir)/livemail.conf" >"$(DESTDIR)$(sysconfdir)/livemail.conf.tmp"
	mv "$(DESTDIR)$(sysconfdir)/livemail.conf.tmp" "$(DESTDIR)$(sysconfdir)/livemail.conf"
.PHONY: install-livemail-conf-datadir
